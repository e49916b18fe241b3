# Two arrows of `move`: one leaves the fixed charging base, one goes between
# halls. They still make one action move(?point1 ?point2).
name: rounds
robot: clarc
types:
  - name: point
objects:
  - name: charging_base
    type: point
    fixed: true
  - name: hall1
    type: point
  - name: hall2
    type: point
predicates:
  - name: robot_at
    parameters: [point]
  - name: visited
    parameters: [point]
states:
  - id: at_base
    facts:
      - (robot_at charging_base)
  - id: in_hall1
    facts:
      - (robot_at hall1)
  - id: in_hall2
    facts:
      - (robot_at hall2)
actions:
  - id: leave_base
    name: move
    source: at_base
    target: in_hall1
    add:
      - (robot_at hall1)
      - (visited hall1)
    delete:
      - (robot_at charging_base)
  - id: next_hall
    name: move
    source: in_hall1
    target: in_hall2
    add:
      - (robot_at hall2)
      - (visited hall2)
    delete:
      - (robot_at hall1)
problems:
  - name: both_halls
    initial:
      - (robot_at charging_base)
    goals:
      - (visited hall2)
rules:
  high_to_low: |
    High: move(point1, point2)
    Lows: move($point2)
