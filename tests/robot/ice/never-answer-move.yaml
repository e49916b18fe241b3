name: the robot never finishes a move
description: keeps a command pending, so an agent killed meanwhile leaves one to fail
faults:
  - command: move
    never_answer: true
