stylc: 1
layers: [ { behavior: silhouette } ]
---
stylc: 1
