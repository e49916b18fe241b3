# comments are not kept once the API writes
timezone: Europe/Madrid
entries:
  - {id: menu, usecase: announcer, label: menu, at: "12:45", except: [2026-12-18]}
