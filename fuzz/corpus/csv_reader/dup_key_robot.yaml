name: mini
description: first
link:
  default_timeout: 10s
description: second
