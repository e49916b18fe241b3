entries:
  - id: menu
    usecase: announcer
    at: "12:45"
    timezone: Europe/Madird
