package ua.lab4.gles.desktop.gl

import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * The app's [LightingRenderer] driven headless: an EGL context on Mesa, an offscreen [width] × [height] target,
 * the GL calls checked by [CheckedGl] unless [checked] is false (the benchmark). Used by `./lab4 shots`, the
 * rendering tests and the benchmark. One thread; [close] destroys the context.
 */
class HeadlessRenderer(
    val width: Int,
    val height: Int,
    highPrecision: Boolean = false,
    checked: Boolean = true,
    /**
     * The light point's size in pixels ([ua.lab4.gles.engine.render.LightPoint]: the app passes 10 dp for its screen).
     */
    lightPointPixels: Float = ua.lab4.gles.engine.render.LightPoint.MIN_PIXELS,
    counting: Boolean = false
) : AutoCloseable {
    val context = HeadlessContext()
    private val target = OffscreenTarget(width, height)

    /** Counts the renderer's GL calls (CountingGl) when [counting]: the benchmark's call counts; slower. */
    val counter: CountingGl? = if (counting) CountingGl(LwjglGl()) else null
    private val gl: Gl = counter?.counted ?: if (checked) CheckedGl(LwjglGl()) else LwjglGl()

    /** The renderer under test; its [LightingRenderer.lab] holds the scenes. */
    val renderer = LightingRenderer(gl, LightingLab(), highPrecision, lightPointPixels)
    val lab: LightingLab get() = renderer.lab

    init {
        target.bind()
        renderer.onSurfaceCreated()
        renderer.onSurfaceChanged(width, height)
    }

    /** Draws [mode] at [timeSeconds] without reading back (the benchmark). */
    fun draw(mode: Mode, timeSeconds: Float = 0f) {
        lab.select(mode)
        context.makeCurrent()
        target.bind()
        renderer.drawFrame(timeSeconds)
    }

    /** Draws [mode] at [timeSeconds] and reads the picture back; throws if the renderer failed (shader, GL error). */
    fun render(mode: Mode, timeSeconds: Float = 0f): RgbaImage {
        renderer.failure?.let { throw IllegalStateException("renderer failed: $it") }
        draw(mode, timeSeconds)
        renderer.failure?.let { throw IllegalStateException("renderer failed while drawing $mode: $it") }
        return target.read()
    }

    override fun close() {
        context.makeCurrent()
        renderer.release()
        target.close()
        context.close()
    }

    companion object {
        /** The frame `shots` and `bench` render unless asked otherwise: a 1080 × 2400 phone screen in portrait. */
        const val PHONE_WIDTH = 1080
        const val PHONE_HEIGHT = 2400

        /** The same as `--size` takes it. */
        const val PHONE_SIZE = "${PHONE_WIDTH}x$PHONE_HEIGHT"
    }
}
