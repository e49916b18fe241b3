entries:
