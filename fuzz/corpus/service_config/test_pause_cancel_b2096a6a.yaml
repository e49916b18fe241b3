usecases:
  announcer: {estimate: 10m}
  reminder: {estimate: 10m}
