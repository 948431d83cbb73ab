// LD_PRELOADed by scripts/test-sanitized.sh: dlclose() does nothing. The Vulkan loader unloads
// lavapipe and the layers at vkDestroyInstance, before LeakSanitizer runs at exit; their leaks then
// show as "<unknown module>" and lsan.supp (which names those libraries) cannot match them.
// Keeping every library mapped lets LSan name the module, so only driver leaks are suppressed.
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
