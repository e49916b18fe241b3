entries:
  - {id: x, usecase: y, at: "1:05", deadline: 1ms, after_downtime: {late: 2h}}
  - {id: z, usecase: y, at: "23:59", except: [1970-01-01, 9999-12-31, 2026-02-29]}
