entries:
  - id: menu
    usecase: announcer
    at: "12:45"
    after_downtime: later
