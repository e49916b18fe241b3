world: robot_at
