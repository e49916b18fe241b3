idle:
  usecase: charge
  when: battery_level ~ 20
