usecases:
  announcer: {priority: 99999999999999999999}
