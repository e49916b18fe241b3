entries:
  - {id: menu, usecase: announcer}
