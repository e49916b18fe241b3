name: mini
link:
  default_timeout: soon
