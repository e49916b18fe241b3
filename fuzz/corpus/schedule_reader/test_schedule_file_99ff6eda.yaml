entries:
  - {id: visit, usecase: videocall, once: "2026-12-24T16:00:00"}
