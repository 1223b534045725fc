// The G-buffer's surface id in normal.w (brume/render/gbuffer_surface.hpp): 0 sky, 1 opaque,
// 2 + i translucent material i of GpuScene::translucent_materials().
bool brume_is_surface(float id) { return id > 0.5; }
int brume_translucent_index(float id) { return id > 1.5 ? int(id - 1.5) : -1; }
