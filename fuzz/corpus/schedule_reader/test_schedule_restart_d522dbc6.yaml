entries:
  - {id: far, usecase: announcer, label: far round, robot: clarc9, at: "12:30"}
