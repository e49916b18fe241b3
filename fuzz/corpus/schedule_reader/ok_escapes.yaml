entries:
  - {id: a, usecase: b, at: "10:00", label: "\u00e9t\u00e9 \"quoted\" #not-a-comment", requester: "line\nbreak"}
