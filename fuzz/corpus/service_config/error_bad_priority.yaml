usecases:
  announcer: {priority: high}
