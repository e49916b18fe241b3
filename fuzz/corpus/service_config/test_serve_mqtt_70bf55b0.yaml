usecases:
  announcer: {estimate: 1m}
