usecases:
  announcer: {policy: preempt}
  reminder: {policy: abandon}
