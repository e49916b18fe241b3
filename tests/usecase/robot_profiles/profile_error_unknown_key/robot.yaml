name: mini
descripton: typo
