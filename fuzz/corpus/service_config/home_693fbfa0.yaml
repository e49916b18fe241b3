usecases:
  announcer: {priority: 5, policy: preempt, estimate: 10m}
  videocall: {priority: 3, policy: queue, estimate: 15m}
  reminder: {priority: 2, policy: queue, estimate: 10m, label: medication round}
  charge: {estimate: 5m}
idle:
  usecase: charge
  when: battery_level < 20
