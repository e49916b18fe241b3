entries:
  - {id: menu, usecase: announcer, at: "12:45"}
  - {id: menu, usecase: charge, at: "13:00"}
