entries:
  - {id: menu, usecase: announcer, at: "12:45", once: "2026-12-24T16:00:00Z"}
