# How `optio serve examples --robot clarc1=sim` arbitrates between the
# examples' use cases (docs/service.md).
usecases:
  announcer: {priority: 5, policy: preempt, estimate: 10m}
  videocall: {priority: 3, policy: queue, estimate: 15m}
  reminder: {priority: 4, policy: abandon, estimate: 10m, label: medication round}
  search: {priority: 2, policy: preempt, estimate: 20m}
  charge: {priority: 0, estimate: 5m}
idle:
  usecase: charge
  when: battery_level < 20
world: [robot_at]
