timezone: Europe/Madrid
entries:
  - {id: night, usecase: charge, at: "02:30"}
