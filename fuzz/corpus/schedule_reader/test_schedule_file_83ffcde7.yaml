entries:
  - id: call
    usecase: videocall
    objects: [ana:patiant]
    at: "16:00"
