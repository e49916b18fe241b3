name: mini
link:
  timeouts:
    moves: 2m
