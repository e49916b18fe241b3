name: everything the format offers
description: one of each trigger and fault
durations:
  default: 50ms
  move: 2s
variables:
  battery_level: 90
  call_cancelled: false
events:
  - when: start
    set: {person_detected: false}
  - when: {at: 1.5s}
    set: {battery_level: 15}
  - when: {after: "move(hall_call)", nth: 2}
    set: {person_detected: true}
  - when: {during: say, delay: 10ms}
    set: {call_cancelled: true}
  - when: {fact: "(robot_at  Hall_Call)"}
    stuck: true
  - when: {at: 10s}
    malformed: ["{not json"]
faults:
  - command: move(hall_call)
    fail: 2
    reason: door closed
  - command: start_videocall
    never_answer: true
