usecase:
  announcer: {}
