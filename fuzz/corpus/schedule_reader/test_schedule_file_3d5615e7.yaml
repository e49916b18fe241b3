entries:
  - id: menu
    usecase: announcer
    at: "12:45"
    except: [2026-12-25, 2026-13-01]
