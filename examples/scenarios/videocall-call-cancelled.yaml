# The paper's field-trial test: the relatives cancel the video call while the
# robot is identifying the patient. The robot must give up the call and go
# back to its charging base.
#   optio run examples/usecases/videocall.yaml --scenario examples/scenarios/videocall-call-cancelled.yaml
name: call cancelled during identification
durations:
  default: 200ms
  move: 2s
  identify_person: 1s
variables:
  call_cancelled: false
events:
  - when: {during: identify_person, delay: 500ms}
    set: {call_cancelled: true}
