timezone: Europe/Madrid
entries:
  - {id: madrid, usecase: announcer, at: "12:45"}
  - {id: new-york, usecase: announcer, at: "12:45", timezone: America/New_York}
  - {id: visit, usecase: videocall, once: "2026-12-17T16:00:00+01:00"}
