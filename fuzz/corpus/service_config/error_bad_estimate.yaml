usecases:
  announcer: {estimate: 0s}
