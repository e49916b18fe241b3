usecases:
  announcer: {policy: preempt, estimate: 1m}
