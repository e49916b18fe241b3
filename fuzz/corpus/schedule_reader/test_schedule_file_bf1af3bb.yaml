entries:
  - {usecase: announcer, at: "12:45"}
