# The robot gets stuck on its way to the hall and never reports back.
name: robot stuck while moving
durations:
  move: 3s
events:
  - when: {during: move, delay: 1s}
    stuck: true
