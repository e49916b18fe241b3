name: mini
link: 30s
