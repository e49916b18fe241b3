# Navigation to the announcement hall fails twice (a door is closed), and the
# first video call never answers: the executor replans each time.
name: failures and a silent command
faults:
  - command: move(hall_announce)
    fail: 2
    reason: door closed
  - command: start_videocall
    never_answer: true
