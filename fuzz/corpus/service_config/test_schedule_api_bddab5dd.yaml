usecases:
  announcer: {estimate: 2m}
