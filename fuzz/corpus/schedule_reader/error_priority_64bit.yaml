entries:
  - {id: menu, usecase: announcer, at: "12:45", priority: 99999999999999999999}
