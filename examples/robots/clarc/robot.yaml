# CLARC, the social robot of the paper's field trials (Figure 13), as Optio
# sees it: what it can do (LowActions.csv), what it perceives (Variables.csv),
# what it can say (Speech.csv) and its animations (Animations.csv).
# Format: docs/robot-profile.md
name: clarc
description: >-
  CLARC social robot (RoboComp/CORTEX) with a tablet, used for menu
  announcements and video calls in a retirement home.
link:
  default_timeout: 30s
  timeouts:
    move: 180s             # navigation between halls can be slow
    say: 60s               # the menu is long
    start_videocall: 60s
    finish_videocall: 20s
    detect_person: 120s
    identify_person: 60s
    request_disinfection: 600s
    print: 2s
  # Failure policy (docs/executor.md): a failed move is tried twice more,
  # after 2 s and 4 s, before the executor gives that move up for the run.
  retries:
    move: 2
  retry_backoff: 2s
