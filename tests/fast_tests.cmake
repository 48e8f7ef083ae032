# The `fast` label: unit tests of the kernel, the config reader and
# registry, the tire models and the loaders that need no plugin library and
# run in seconds, so that scripts/run-sanitize.sh can build and run them
# under ASan and UBSan in a few minutes (`ctest -L fast`).
set(MOTIVE_FAST_TESTS
  # kernel: the factorization, shafts and model checks (its simulations of
  # joints and force elements take minutes under ASan in Debug: left out)
  test_sparse_ldl test_min_fill_order test_exp_map test_contact_cylinder_box test_shafts test_model_errors
  # the band sprocket's tooth-notch geometry
  test_tracks_band_tooth_contact
  # the CSV rows' number formatting
  test_channel_table
  # config reading and the registry's parameter checks
  test_registry_plugin_api test_registry_config_reader test_registry_config_tree test_registry_validate
  # tire models and the .tir reader
  test_tir_file test_pac02_model test_pac89_model test_fiala test_tmsimple test_tmeasy_model test_lugre_model
  # driver data and path files, and every input that ever crashed a loader
  test_bezier_path test_driver_data test_fuzz_regressions
  # the live view's checks of hostile messages (motive run --live)
  test_live_protocol)
