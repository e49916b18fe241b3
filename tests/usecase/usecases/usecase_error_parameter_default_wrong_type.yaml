# expect: usecase.wrong-argument-type 56:18 resident
name: tiny
robot: clarc
types:
  - name: point
  - name: patient
objects:
  - name: base
    type: point
  - name: hall
    type: point
  - name: anna
    type: patient
predicates:
  - name: robot_at
    parameters: [point]
  - name: greeted
    parameters: [patient]
  - name: call_cancelled
    parameters: [patient]
functions:
  - name: battery
    parameters: []
states:
  - id: at_base
    label: At the base
    facts:
      - (robot_at base)
  - id: in_hall
    label: In the hall
    facts:
      - (robot_at hall)
  - id: greeting
    facts:
      - (robot_at hall)
      - (greeted anna)
actions:
  - id: go
    name: move
    source: at_base
    target: in_hall
  - id: greet
    name: greet
    source: in_hall
    target: greeting
options:
  - name: visit
    colour: "#112233"
    states: [at_base, in_hall]
    actions: [go]
problems:
  - name: visit
    parameters:
      - name: resident
        object: anna
        default: hall
    initial:
      - (robot_at base)
      - (= (battery) 100)
    goals:
      - (greeted anna)
rules:
  high_to_low: |
    High: move(point1, point2)
    Lows: move($point2)
    High: greet(point1, patient1)
    Lows: say("greeting")
