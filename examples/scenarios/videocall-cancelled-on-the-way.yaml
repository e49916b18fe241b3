# The call is cancelled while the robot drives to the call room: no action in
# progress names the patient, so `$patient` in the low-to-high rule is the one
# patient the plan is about.
name: call cancelled on the way to the call room
durations:
  default: 200ms
  move: 2s
events:
  - when: {during: move(hall_call), delay: 1s}
    set: {call_cancelled: true}
