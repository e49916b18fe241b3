name: mini
description: A small robot for the tests
link:
  default_timeout: 10s
  timeouts:
    move: 2m
    say: 1500ms
  mqtt_topic: robots/mini
