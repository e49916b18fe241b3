name: a duration too long to hold
durations:
  move: 99999999999999999999s
