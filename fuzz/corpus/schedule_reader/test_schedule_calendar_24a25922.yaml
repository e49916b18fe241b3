timezone: UTC
entries:
  - id: gym
    usecase: announcer
    at: "09:00"
    days: [thu, mon]
    except: [2026-12-21]
