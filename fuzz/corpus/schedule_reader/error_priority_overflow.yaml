entries:
  - {id: menu, usecase: announcer, at: "12:45", priority: 1e999}
