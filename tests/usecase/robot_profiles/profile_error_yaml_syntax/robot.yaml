name: mini
link: [10s, 
