name: mini
link:
  timeouts:
    move: 2m
    move: 3m
