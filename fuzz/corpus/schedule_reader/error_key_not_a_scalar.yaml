entries:
  - ? [id]
    : x
