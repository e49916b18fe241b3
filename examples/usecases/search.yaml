name: search
robot: clarc
description: |
  A search over halls. The robot must find a resident and call them, but
  does not know which of three halls they are in: each hall is a candidate
  (maybe_in). The robot looks in a hall; when nobody is there the
  low-to-high rule deletes that candidate. No action changes maybe_in (a
  static predicate), yet the observation reaches the next plan: the planner
  is re-grounded from the belief and the robot tries the next hall. When the
  resident is found the robot calls them and goes back to its base. See
  docs/executor.md, "The world as observed wins".
types:
  - name: point
  - name: person
objects:
  - name: charging_base
    type: point
  - name: hall_01
    type: point
  - name: hall_02
    type: point
  - name: hall_03
    type: point
  - name: resident07
    type: person
predicates:
  - name: robot_at
    parameters: [point]
  - name: maybe_in
    parameters: [person, point]
    description: The person may be in this hall (only observations change it)
  - name: person_found
    parameters: [person]
  - name: person_called
    parameters: [person]
states:
  - id: at_base
    label: At the charging base
    position: {x: 0, y: 0}
    facts:
      - (robot_at charging_base)
  - id: in_hall
    label: In a hall where the person may be
    position: {x: 220, y: 0}
    facts:
      - (robot_at hall_01)
      - (maybe_in resident07 hall_01)
  - id: found
    label: Person found
    position: {x: 440, y: 0}
    facts:
      - (robot_at hall_01)
      - (maybe_in resident07 hall_01)
      - (person_found resident07)
  - id: called
    label: Person called
    position: {x: 440, y: 160}
    facts:
      - (person_called resident07)
  - id: ready_to_leave
    label: Ready to go back
    position: {x: 220, y: 160}
    facts:
      - (robot_at hall_01)
actions:
  - id: go_to_hall
    name: move
    source: at_base
    target: in_hall
    add:
      - (robot_at hall_01)
    delete:
      - (robot_at charging_base)
  - id: look
    name: look_for
    source: in_hall
    target: found
    add:
      - (person_found resident07)
  - id: call
    name: call_person
    source: found
    target: called
    add:
      - (person_called resident07)
  - id: go_back
    name: move
    source: ready_to_leave
    target: at_base
    add:
      - (robot_at charging_base)
    delete:
      - (robot_at hall_01)
options:
  - name: search
    colour: "#1f77b4"
    description: Look in a hall, call the person when found, go back
    states: [at_base, in_hall, found, called, ready_to_leave]
    actions: [go_to_hall, look, call, go_back]
problems:
  - name: three_halls
    description: resident07 may be in any of three halls
    initial:
      - (robot_at charging_base)
      - (maybe_in resident07 hall_01)
      - (maybe_in resident07 hall_02)
      - (maybe_in resident07 hall_03)
    goals:
      - (person_called resident07)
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
    High: look_for(point1, person1)
    Lows: print("LOOK_FOR " + $person1 + " IN " + $point1)
            detect_person()
    High: call_person(point1, person1)
    Lows: print("CALL " + $person1 + " IN " + $point1)
            say("call_patient")
  low_to_high: |
    If: $person_detected is false
        del(maybe_in $person $point, state_pddl)
        del(person_found $person, state_pddl)
fallback:
  goals:
    - (robot_at charging_base)
