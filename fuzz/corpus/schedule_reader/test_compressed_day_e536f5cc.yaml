# The home's day, in Madrid.
timezone: Europe/Madrid
entries:
  - id: menu
    usecase: announcer
    label: announcer
    requester: the kitchen
    at: "12:45"
  - id: medication-noon
    usecase: reminder
    label: medication round
    at: "12:50"
    deadline: 10m
