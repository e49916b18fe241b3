entries:
  - id: menu
    usecase: announcer
    at: noon
