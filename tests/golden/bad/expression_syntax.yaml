stylc: 1
layers:
  - behavior: "diffuse("
  - behavior: "silhouette +  curvature"
  - behavior: "map(silhouette,, m)"
  - behavior: "screen(silhouette curvature)"
  - behavior: ""
  - behavior: "(silhouette"
  - behavior: "1.2.3 * silhouette"
  - behavior: "silhouette * "
  - behavior: "silhouette @ 2"
