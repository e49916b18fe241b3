timezone: ../../../etc/passwd
