name: r
link:
  default_retries: 11
