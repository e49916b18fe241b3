name: announcer
robot: clarc
description: |
  The robot waits at its charging base until the menu has to be announced,
  goes to the main hall, plays a sound to notify its arrival, states the menu
  and goes back to the charging base (the paper's first use case, Figure 10).
types:
  - name: point
objects:
  - name: charging_base
    type: point
    description: Where the robot rests and charges
  - name: hall_announce
    type: point
    description: The main hall, where the menu is announced
predicates:
  - name: robot_at
    parameters: [point]
    description: The robot is at this point
  - name: sound_played
    parameters: [point]
    description: The arrival sound was played here
  - name: menu_said
    parameters: [point]
    description: The menu was announced here
states:
  - id: at_base
    label: At the charging base
    position: {x: 0, y: 0}
    facts:
      - (robot_at charging_base)
  - id: in_hall
    label: In the hall
    position: {x: 220, y: 0}
    facts:
      - (robot_at hall_announce)
  - id: arrival_announced
    label: Arrival announced
    position: {x: 440, y: 0}
    facts:
      - (robot_at hall_announce)
      - (sound_played hall_announce)
  - id: menu_announced
    label: Menu announced, ready to leave
    position: {x: 440, y: 160}
    facts:
      - (robot_at hall_announce)
actions:
  - id: go_to_hall
    name: move
    source: at_base
    target: in_hall
  - id: notify_arrival
    name: play_sound
    source: in_hall
    target: arrival_announced
  - id: announce_menu
    name: say_menu
    source: arrival_announced
    target: menu_announced
    add:
      - (menu_said hall_announce)
  - id: go_back
    name: move
    source: menu_announced
    target: at_base
options:
  - name: announce the menu
    colour: "#1f77b4"
    description: From the base to the hall, announce, and back
    states:
      - at_base
      - in_hall
      - arrival_announced
      - menu_announced
    actions:
      - go_to_hall
      - notify_arrival
      - announce_menu
      - go_back
problems:
  - name: lunch
    description: Announce the lunch menu in the main hall
    initial:
      - (robot_at charging_base)
    goals:
      - (menu_said hall_announce)
      - (robot_at charging_base)
rules:
  high_to_low: |
    High: move(point1, point2)
    Lows: print("MOVE TO " + $point2)
            move($point2)
    High: move(point1, point2), $point2 is charging_base
    Lows: print("MOVE TO " + $point2)
            say("rest")
            move($point2)
    High: say_menu(point)
    Lows: print("SAY_MENU " + $point)
            say("menu")
    High: play_sound(point1)
    Lows: print("PLAY_SOUND")
            playSound()
fallback:
  goals:
    - (robot_at charging_base)
