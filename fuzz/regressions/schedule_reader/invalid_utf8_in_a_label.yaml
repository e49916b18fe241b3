# The home's day, in Madrid.
timezone: Europe/Madrid
entries:
  - id: menu
    usecase: announcer
    label: announcer
    requester: the kitchen
    at: "12:45"
  - id: medicationDnoon
    usecase: reminder
    label: meñication round
    at: "12:50"
    deadline: 10m
