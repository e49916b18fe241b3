timezone: Europe/Madrid
entries:
  - {id: gap, usecase: charge, at: "02:30", days: [sun, sun, mon]}
  - {id: once, usecase: charge, once: "2026-03-29T02:30:00+14:00", timezone: Pacific/Kiritimati}
  - {id: leap, usecase: charge, once: "2028-02-29T23:59:59-12:00", except: [2028-02-29]}
