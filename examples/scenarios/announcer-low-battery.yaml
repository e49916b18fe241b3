# The battery runs low while the robot announces the menu (variable battery_level).
# With a use case whose actions need battery (see tests/executor/fixtures), the
# robot goes to charge first.
name: battery drops to 15 percent
variables:
  battery_level: 80
events:
  - when: {after: playSound}
    set: {battery_level: 15}
