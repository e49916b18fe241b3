entries:
  - {id: menu, usecase: announcer, at: "12:45", earliest_start: "2026-12-17T12:00:00Z"}
