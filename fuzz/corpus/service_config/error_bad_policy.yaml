usecases:
  announcer: {policy: later}
