idle:
  usecase: charge
  when: battery_level < 1e999
