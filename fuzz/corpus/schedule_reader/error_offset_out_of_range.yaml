entries:
  - {id: x, usecase: y, once: "2026-12-24T16:00:00+25:00"}
