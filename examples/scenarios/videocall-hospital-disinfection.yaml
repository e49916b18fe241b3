# The hospital variant: the staff confirm the disinfection a little after the
# robot asks for it (variable disinfected).
#   optio run examples/usecases/videocall-hospital.yaml --scenario examples/scenarios/videocall-hospital-disinfection.yaml
name: staff disinfect the robot after the call
durations:
  default: 200ms
  move: 2s
  request_disinfection: 5s
variables:
  disinfected: false
events:
  - when: {after: request_disinfection}
    set: {disinfected: true}
