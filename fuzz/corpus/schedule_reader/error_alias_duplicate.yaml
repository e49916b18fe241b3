entries:
  - &e {id: a, usecase: b, at: "10:00"}
  - *e
