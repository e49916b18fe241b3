# expect: usecase.wrong-arity 68:9 twice
name: announcements
robot: clarc
types:
  - name: point
objects:
  - name: base
    type: point
  - name: hall
    type: point
predicates:
  - name: robot_at
    parameters: [point]
functions:
  - name: battery_level
    parameters: []
  - name: announcements
    parameters: [point]
states:
  - id: at_base
    label: At the base
    facts:
      - (robot_at base)
  - id: in_hall
    label: In the hall
    facts:
      - (robot_at hall)
actions:
  - id: go_to_hall
    name: move
    source: at_base
    target: in_hall
    add:
      - (robot_at hall)
    delete:
      - (robot_at base)
    numeric:
      - (decrease (battery_level) 10)
  - id: go_back
    name: move
    source: in_hall
    target: at_base
    add:
      - (robot_at base)
    delete:
      - (robot_at hall)
    numeric:
      - (decrease (battery_level) 10)
  - id: announce
    name: announce
    source: in_hall
    target: in_hall
    numeric:
      - (increase (announcements hall) 1)
      - (decrease (battery_level) 5)
problems:
  - name: twice
    parameters:
      - name: place
        object: hall
        default: hall
    initial:
      - (robot_at base)
      - (= (battery_level) 100)
      - (= (announcements hall) 0)
    goals:
      - (robot_at base)
      - (>= (announcements) 2)
rules:
  high_to_low: |
    High: move(point1, point2)
    Lows: move($point2)
    High: announce(point)
    Lows: say("menu")
fallback:
  goals:
    - (robot_at base)
    - (<= 10 (battery_level))
