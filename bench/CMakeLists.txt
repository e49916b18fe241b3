# benchmark drivers are added by each module (bench/<module>/)
