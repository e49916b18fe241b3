entries:
  - {id: menu, usecase: announcer, at: "25:00"}
