# The checkpoint example: the patient walks away while the call is running.
# The robot restarts from the checkpoint "in the call room with the patient":
# it detects and identifies the patient again and restarts the call.
#   optio run examples/usecases/videocall-checkpoint.yaml --scenario examples/scenarios/videocall-person-left.yaml
name: person leaves during the call
durations:
  default: 200ms
  move: 2s
  start_videocall: 1s
variables:
  person_left: false
events:
  - when: {during: start_videocall, delay: 500ms}
    set: {person_left: true}
  # Back with the robot: the value goes back to false before the second call.
  - when: {after: detect_person, nth: 2}
    set: {person_left: false}
