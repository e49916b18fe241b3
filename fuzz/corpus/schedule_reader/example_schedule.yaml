# What `optio serve examples --robot clarc1=sim` does by itself every day
# (docs/service.md, "Schedules"). Times are local to the time zone.
timezone: Europe/Madrid
entries:
  # The menu, announced in the hall before lunch.
  - id: menu
    usecase: announcer
    label: menu announcement
    requester: the kitchen
    at: "12:45"
    except: [2026-12-25]
    after_downtime: skip
  # The medication round, morning and evening: it may run late, but not by
  # more than half an hour, and it must end within an hour of its time.
  - id: medication-morning
    usecase: reminder
    label: morning medication round
    requester: the nurse station
    at: "09:00"
    deadline: 60m
    after_downtime: {late: 30m}
  - id: medication-evening
    usecase: reminder
    label: evening medication round
    requester: the nurse station
    at: "21:00"
    deadline: 60m
    after_downtime: {late: 30m}
