stylc: 1
layers: [ { behavior: silhouette } ]
---
,
