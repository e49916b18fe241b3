usecases:
  announcer: &a {priority: 5, label: "the menu"}
  menu: *a
world: [robot_at, battery, "in hall"]
idle: {usecase: charge, problem: charge, when: "  battery_level   !=   -0.5 "}
