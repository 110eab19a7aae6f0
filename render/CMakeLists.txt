# render: off-screen OSMesa renderer of world snapshots, PNG frame export.
