name: r
link:
  retries:
    moves: 2
