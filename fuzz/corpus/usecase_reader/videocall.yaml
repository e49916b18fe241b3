name: videocall
robot: clarc
description: |
  At call time the robot leaves its base, goes to the hall where the patient
  spends the day, calls them and asks them to follow, goes to the call room,
  detects and identifies the patient, holds the video call, says goodbye and
  goes back to its base (the paper's second use case, Figure 12). If the
  relatives cancel the call, the "call cancelled" option ends it and the robot
  goes back to the base.
types:
  - name: point
  - name: patient
objects:
  - name: charging_base
    type: point
  - name: hall_announce
    type: point
    description: The hall where the patient spends the day
  - name: hall_tv
    type: point
    description: Another hall, where this patient is not
  - name: hall_call
    type: point
    description: The room where video calls are held
  - name: patient01
    type: patient
predicates:
  - name: robot_at
    parameters: [point]
  - name: robot_free
    parameters: []
    description: The robot is not attending anybody and may leave
  - name: current_patient
    parameters: [patient]
    description: The patient whose relatives booked the call
  - name: in_hall
    parameters: [patient, point]
    description: Where the patient may be found
  - name: call_room
    parameters: [point]
  - name: patient_called
    parameters: [patient]
  - name: patient_detected
    parameters: [patient]
  - name: patient_identified
    parameters: [patient]
  - name: in_call
    parameters: [patient]
  - name: call_finished
    parameters: [patient]
  - name: attended
    parameters: [patient]
    description: The patient's call is over (held or cancelled)
  - name: call_cancelled
    parameters: [patient]
    description: Set by the robot when the relatives cancel the call
states:
  - id: at_base
    label: At the charging base
    position: {x: 0, y: 0}
    facts:
      - (robot_at charging_base)
      - (robot_free)
  - id: searching
    label: Looking for the patient
    position: {x: 220, y: 0}
    facts:
      - (robot_at hall_announce)
      - (robot_free)
      - (current_patient patient01)
      - (in_hall patient01 hall_announce)
  - id: patient_called
    label: Patient called, leaving the hall
    position: {x: 440, y: 0}
    facts:
      - (robot_at hall_announce)
      - (robot_free)
  - id: in_call_room
    label: In the call room with the patient
    position: {x: 660, y: 0}
    facts:
      - (patient_called patient01)
      - (robot_at hall_call)
      - (call_room hall_call)
  - id: patient_detected
    label: Patient detected
    position: {x: 660, y: 160}
    facts:
      - (patient_detected patient01)
  - id: patient_identified
    label: Patient identified
    position: {x: 440, y: 160}
    facts:
      - (patient_identified patient01)
  - id: in_call
    label: Video call in progress
    position: {x: 220, y: 160}
    facts:
      - (in_call patient01)
  - id: call_finished
    label: Call finished
    position: {x: 0, y: 160}
    facts:
      - (call_finished patient01)
  - id: ready_to_leave
    label: Ready to go back
    position: {x: 0, y: 320}
    facts:
      - (robot_at hall_call)
      - (robot_free)
  - id: call_cancelled
    label: Call cancelled
    position: {x: 440, y: 320}
    facts:
      - (call_cancelled patient01)
  - id: call_abandoned
    label: Call abandoned, robot free
    position: {x: 660, y: 320}
    facts:
      - (attended patient01)
      - (robot_free)
actions:
  - id: go_to_hall
    name: move
    source: at_base
    target: searching
    add:
      - (robot_at hall_announce)
    delete:
      - (robot_at charging_base)
  - id: call
    name: call_patient
    source: searching
    target: patient_called
    add:
      - (patient_called patient01)
  - id: go_to_call_room
    name: move
    source: patient_called
    target: in_call_room
    add:
      - (robot_at hall_call)
    delete:
      - (robot_at hall_announce)
  - id: detect
    name: detect_patient
    source: in_call_room
    target: patient_detected
    add:
      - (patient_detected patient01)
    delete:
      - (robot_free)
  - id: identify
    name: identify_patient
    source: patient_detected
    target: patient_identified
  - id: start_call
    name: start_videocall
    source: patient_identified
    target: in_call
  - id: finish_call
    name: finish_videocall
    source: in_call
    target: call_finished
    add:
      - (call_finished patient01)
    delete:
      - (in_call patient01)
  - id: bye
    name: say_bye
    source: call_finished
    target: ready_to_leave
    add:
      - (attended patient01)
      - (robot_free)
  - id: go_back
    name: move
    source: ready_to_leave
    target: at_base
    add:
      - (robot_at charging_base)
    delete:
      - (robot_at hall_call)
  - id: cancel
    name: cancel_call
    source: call_cancelled
    target: call_abandoned
    add:
      - (attended patient01)
      - (robot_free)
    delete:
      - (call_cancelled patient01)
      - (in_call patient01)
options:
  - name: videocall
    colour: "#2ca02c"
    description: Find the patient, hold the call, go back
    states:
      - at_base
      - searching
      - patient_called
      - in_call_room
      - patient_detected
      - patient_identified
      - in_call
      - call_finished
      - ready_to_leave
    actions:
      - go_to_hall
      - call
      - go_to_call_room
      - detect
      - identify
      - start_call
      - finish_call
      - bye
      - go_back
  - name: call cancelled
    colour: "#d62728"
    description: The relatives cancelled; stop and free the robot
    states:
      - call_cancelled
      - call_abandoned
    actions:
      - cancel
events:
  - predicate: call_cancelled
    recovery: handlers
    description: The relatives cancelled the call (variable call_cancelled)
problems:
  - name: call
    description: A video call for patient01, who spends the day in hall_announce
    parameters:
      - name: patient
        object: patient01
        default: patient01
        description: Who the call is for
      - name: hall
        object: hall_announce
        default: hall_announce
        description: The hall where they spend the day
    initial:
      - (robot_at charging_base)
      - (robot_free)
      - (current_patient patient01)
      - (in_hall patient01 hall_announce)
      - (call_room hall_call)
    goals:
      - (attended patient01)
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
    High: call_patient(point1, patient1)
    Lows: print("CALL_PATIENT " + $patient1 + " IN " + $point1)
            say("call_patient")
            say("follow_me")
    High: detect_patient(patient1, point1)
    Lows: print("DETECT_PATIENT " + $patient1)
            detect_person()
    High: identify_patient(patient1)
    Lows: print("IDENTIFY_PATIENT " + $patient1)
            identify_person($patient1)
    High: start_videocall(patient1)
    Lows: print("START_VIDEOCALL " + $patient1)
            start_videocall($patient1)
    High: finish_videocall(patient1)
    Lows: print("FINISH_VIDEOCALL " + $patient1)
            finish_videocall()
    High: say_bye(patient1)
    Lows: print("SAY_BYE " + $patient1)
            say("bye")
    High: cancel_call(patient1)
    Lows: print("CALL CANCELLED " + $patient1)
            finish_videocall()
            say("call_cancelled")
  low_to_high: |
    If: $call_cancelled is true
        add(call_cancelled $patient, state_pddl)
fallback:
  goals:
    - (robot_at charging_base)
