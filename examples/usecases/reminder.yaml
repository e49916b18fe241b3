name: reminder
robot: clarc
description: |
  A medication reminder. The robot goes to the resident's room, reminds them
  to take their medication and asks on the tablet whether they took it. The
  answer is sensed (variable med_confirmed, an event: every answer counts):
  "no" overrules the predicted "attended", counts a refusal and the robot
  reminds again; after two refusals it calls the nurse. Then it goes back to
  its base. See docs/executor.md, "The world as observed wins".
types:
  - name: point
  - name: resident
objects:
  - name: charging_base
    type: point
  - name: room_101
    type: point
    description: The resident's room
  - name: resident01
    type: resident
predicates:
  - name: robot_at
    parameters: [point]
  - name: lives_in
    parameters: [resident, point]
    description: Where the resident is at medication time
  - name: reminded
    parameters: [resident]
    description: The robot has just reminded the resident
  - name: attended
    parameters: [resident]
    description: The resident took the medication, or a nurse came
  - name: nurse_called
    parameters: [resident]
functions:
  - name: refusals
    parameters: [resident]
    description: How often the resident answered "no" (low-to-high rule)
states:
  - id: at_base
    label: At the charging base
    position: {x: 0, y: 0}
    facts:
      - (robot_at charging_base)
  - id: in_room
    label: In the resident's room
    position: {x: 220, y: 0}
    facts:
      - (robot_at room_101)
      - (lives_in resident01 room_101)
    conditions:
      - (< (refusals resident01) 2)
  - id: reminded
    label: Resident reminded
    position: {x: 440, y: 0}
    facts:
      - (robot_at room_101)
      - (lives_in resident01 room_101)
      - (reminded resident01)
  - id: confirmed
    label: Medication taken
    position: {x: 440, y: 160}
    facts:
      - (attended resident01)
  - id: refused_twice
    label: Refused twice
    position: {x: 220, y: 160}
    facts:
      - (robot_at room_101)
      - (lives_in resident01 room_101)
    conditions:
      - (>= (refusals resident01) 2)
  - id: ready_to_leave
    label: Ready to go back
    position: {x: 220, y: 320}
    facts:
      - (robot_at room_101)
actions:
  - id: go_to_room
    name: move
    source: at_base
    target: in_room
    add:
      - (robot_at room_101)
    delete:
      - (robot_at charging_base)
  - id: remind
    name: remind_medication
    source: in_room
    target: reminded
    add:
      - (reminded resident01)
  - id: wait
    name: wait_confirmation
    source: reminded
    target: confirmed
    add:
      - (attended resident01)
    delete:
      - (reminded resident01)
  - id: call_nurse
    name: call_nurse
    source: refused_twice
    target: confirmed
    add:
      - (nurse_called resident01)
      - (attended resident01)
  - id: go_back
    name: move
    source: ready_to_leave
    target: at_base
    add:
      - (robot_at charging_base)
    delete:
      - (robot_at room_101)
options:
  - name: reminder
    colour: "#1f77b4"
    description: Remind, wait for the answer, go back
    states: [at_base, in_room, reminded, confirmed, ready_to_leave]
    actions: [go_to_room, remind, wait, go_back]
  - name: nurse
    colour: "#d62728"
    description: Two refusals; call the nurse
    states: [refused_twice]
    actions: [call_nurse]
problems:
  - name: morning
    description: The morning medication of resident01, in room_101
    initial:
      - (robot_at charging_base)
      - (lives_in resident01 room_101)
      - (= (refusals resident01) 0)
    goals:
      - (attended resident01)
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
    High: remind_medication(point1, resident1)
    Lows: print("REMIND " + $resident1)
            say("medication")
    High: wait_confirmation(point1, resident1)
    Lows: print("WAIT_CONFIRMATION " + $resident1)
            ask_confirmation("confirm_medication")
    High: call_nurse(point1, resident1)
    Lows: print("CALL_NURSE " + $resident1 + " IN " + $point1)
            call_staff("nurse")
  low_to_high: |
    If: $med_confirmed is false
        del(attended $resident, state_pddl)
        increase(refusals $resident, 1)
fallback:
  goals:
    - (robot_at charging_base)
