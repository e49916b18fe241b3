timezone: Europe/Madrid
entries:
  - {id: menu, usecase: announcer, at: "12:45"}
