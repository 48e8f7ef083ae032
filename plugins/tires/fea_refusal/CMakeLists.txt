# Tires ANCFTire, FEATire, ReissnerTire: known, refused (one plugin, three
# templates; fea_tire_refusal.cpp says why).
motive_plugin(motive_fea_tire_refusal fea_tire_refusal.cpp)
