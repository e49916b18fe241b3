name: charge
robot: clarc
description: |
  The robot goes back to its charging base from wherever it is and charges.
  The service runs it as the idle use case: when nothing else is to be done,
  or when the battery runs low (examples/service.yaml).
types:
  - name: point
objects:
  - name: charging_base
    type: point
    description: Where the robot rests and charges
  - name: hall_announce
    type: point
  - name: hall_tv
    type: point
  - name: hall_call
    type: point
  - name: room_101
    type: point
predicates:
  - name: robot_at
    parameters: [point]
  - name: charged
    parameters: [point]
    description: The robot charged at this base
states:
  - id: away
    label: Away from the base
    position: {x: 0, y: 0}
    facts:
      - (robot_at hall_announce)
  - id: at_base
    label: At the charging base
    position: {x: 220, y: 0}
    facts:
      - (robot_at charging_base)
  - id: charged
    label: Charged
    position: {x: 440, y: 0}
    facts:
      - (robot_at charging_base)
      - (charged charging_base)
actions:
  - id: go_to_base
    name: move
    source: away
    target: at_base
  - id: charge
    name: charge
    source: at_base
    target: charged
options:
  - name: charge
    colour: "#2ca02c"
    description: Back to the base, then charge
    states: [away, at_base, charged]
    actions: [go_to_base, charge]
problems:
  - name: charge
    description: Charge at the base (the robot may be anywhere)
    initial:
      - (robot_at charging_base)
    goals:
      - (charged charging_base)
rules:
  high_to_low: |
    High: move(point1, point2)
    Lows: print("MOVE TO " + $point2)
            move($point2)
    High: charge(point1)
    Lows: print("CHARGE AT " + $point1)
            set_eyes("green")
