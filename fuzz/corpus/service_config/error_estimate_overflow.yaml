usecases:
  announcer: {estimate: 99999999999999999999h}
