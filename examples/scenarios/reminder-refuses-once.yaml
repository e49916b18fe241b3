# The resident answers "no", is reminded again and then answers "yes".
#   optio run examples/usecases/reminder.yaml --scenario examples/scenarios/reminder-refuses-once.yaml
name: the resident refuses once, then confirms
durations:
  default: 200ms
  move: 2s
  ask_confirmation: 1s
events:
  - when: {during: ask_confirmation, nth: 1, delay: 500ms}
    set: {med_confirmed: false}
  - when: {during: ask_confirmation, nth: 2, delay: 500ms}
    set: {med_confirmed: true}
