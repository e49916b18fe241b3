# The resident answers "no" twice. Each answer overrules the predicted
# effect of wait_confirmation, so the robot reminds again, and after the
# second "no" (the same value again: med_confirmed is an event) it calls the nurse.
#   optio run examples/usecases/reminder.yaml --scenario examples/scenarios/reminder-refuses-twice.yaml
name: the resident refuses twice
durations:
  default: 200ms
  move: 2s
  ask_confirmation: 1s
events:
  - when: {during: ask_confirmation, nth: 1, delay: 500ms}
    set: {med_confirmed: false}
  - when: {during: ask_confirmation, nth: 2, delay: 500ms}
    set: {med_confirmed: false}
