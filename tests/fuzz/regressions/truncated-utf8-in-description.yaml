stylc: 1
description: "caf√"
layers: [ { behavior: silhouette } ]
