name: a world that knows its places
world:
  point: [charging_base, hall_announce]
  patient: [patient01]
