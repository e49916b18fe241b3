usecases:
  announcer: {estimate: 10m}
