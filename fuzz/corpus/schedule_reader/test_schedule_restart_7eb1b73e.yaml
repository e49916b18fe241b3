timezone: UTC
entries:
  - {id: menu, usecase: announcer, label: menu, at: "12:45", after_downtime: {late: 30m}}
  - {id: lunch, usecase: announcer, label: lunch bell, at: "12:48", after_downtime: {late: 10m}}
  - {id: gym, usecase: announcer, label: gym, at: "12:50"}
  - {id: tea, usecase: announcer, label: tea, at: "13:00", after_downtime: {late: 30m}}
