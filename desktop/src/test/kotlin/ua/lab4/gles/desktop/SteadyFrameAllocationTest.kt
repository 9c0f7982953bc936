package ua.lab4.gles.desktop

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.params.ParameterizedTest
import org.junit.jupiter.params.provider.EnumSource
import ua.lab4.gles.desktop.bench.FrameAllocation
import ua.lab4.gles.desktop.gl.HeadlessRenderer
import ua.lab4.gles.engine.scene.Mode

/**
 * The path `./lab4 bench` measures, for real: [HeadlessRenderer.draw] on the LWJGL backend in a Mesa context, as
 * the bench calls it (the mode selected every frame, no checking decorator), measured by the bench's own
 * [FrameAllocation]. Every mode, with and without the vector probe: 0 bytes per steady frame.
 */
class SteadyFrameAllocationTest : HeadlessRenderTest(HeadlessRenderer(270, 600, checked = false)) {
    @ParameterizedTest
    @EnumSource(Mode::class)
    fun `a steady frame allocates nothing, with and without the probe`(mode: Mode) {
        repeat(WARM_UP) { r.draw(mode, it / 60f) }
        assertEquals(0L, FrameAllocation.bytesPerFrame(FRAMES) { r.draw(mode, 1f + it / 60f) }, "$mode: bytes/frame")
        assertTrue(FrameAllocation.probeNearCentre(r.lab), "$mode: a surface to probe")
        repeat(WARM_UP) { r.draw(mode, it / 60f) }
        assertTrue(r.renderer.probeShown, "$mode: the probe is drawn")
        assertEquals(
            0L,
            FrameAllocation.bytesPerFrame(FRAMES) { r.draw(mode, 1f + it / 60f) },
            "$mode with the probe: bytes/frame"
        )
        r.lab.clearProbe()
    }

    private companion object {
        const val WARM_UP = 200
        const val FRAMES = 300
    }
}
