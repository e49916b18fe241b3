name: typo in a fault
faults:
  - command: move
    fails: 2
