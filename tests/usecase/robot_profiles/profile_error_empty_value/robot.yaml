name: mini
description:
