stylc: 1
layers:
  - name: "í €"
    behavior: silhouette
