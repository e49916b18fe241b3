entries:
  - id: menu
    usecase: anouncer
    at: "12:45"
