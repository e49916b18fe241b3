timezone: Europe/Madrid
entries:
  - id: menu
    usecase: announcer
    label: "12:45 menu"
    priority: 5
    at: "12:45"
    days: [mon, tue]
    except: [2026-12-25]
    deadline: 10m
    after_downtime: {late: 30m}
  - id: call
    usecase: videocall
    objects: [ana:patient]
    init: ["(in_hall ana hall_tv)"]
    once: 2026-12-24T16:00:00+01:00
    timezone: UTC
