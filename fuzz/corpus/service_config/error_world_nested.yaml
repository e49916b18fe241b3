world: [[robot_at]]
