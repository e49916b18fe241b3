# Nobody in the first two halls the robot looks in; the resident is in the
# third. person_detected is an event: the second "false" counts too.
#   optio run examples/usecases/search.yaml --scenario examples/scenarios/search-found-in-last-hall.yaml
name: found in the last hall visited
durations:
  default: 200ms
  move: 2s
  detect_person: 1s
events:
  - when: {after: detect_person, nth: 1}
    set: {person_detected: false}
  - when: {after: detect_person, nth: 2}
    set: {person_detected: false}
  - when: {after: detect_person, nth: 3}
    set: {person_detected: true}
