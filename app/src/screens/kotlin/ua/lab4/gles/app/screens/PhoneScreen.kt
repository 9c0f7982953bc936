package ua.lab4.gles.app.screens

import android.graphics.Bitmap
import android.graphics.Canvas
import android.graphics.Color
import android.graphics.Rect
import android.view.View
import java.io.File
import org.robolectric.Robolectric
import org.robolectric.Shadows.shadowOf
import ua.lab4.gles.app.MainActivity
import ua.lab4.gles.app.gl.LabSurfaceView
import ua.lab4.gles.app.screen.ModeUi
import ua.lab4.gles.engine.render.LightPoint
import ua.lab4.gles.engine.scene.Mode
import ua.lab4.gles.engine.scene.ScreenRecord

/**
 * One phone screen drawn by the real framework (Robolectric's native graphics): MainActivity in [mode], laid out with
 * the system bars' insets dispatched as Android 15+ does for an edge-to-edge app, the decor view drawn into a Bitmap,
 * then the bars ([SystemBars]: 3-button navigation, or [gestureNavigation]) painted over it the way the system draws
 * them. The GL view cannot draw here (no surface):
 * it is made transparent, so its rectangle ([glRect]) stays see-through for the engine's frame (ComposeScreensMain puts
 * it underneath). Call on the test (UI) thread of a Robolectric test with the device qualifiers already set.
 */
class PhoneScreen(
    val mode: Mode,
    val landscape: Boolean,
    /** Also open the workbench panel, switch the probe on and probe the point [probeWorld] projects to. */
    val workbench: Boolean = false,
    /** A world point to probe (the Pyramid's front face by default) when [workbench]. */
    val probeWorld: org.joml.Vector3fc = org.joml.Vector3f(0.1f, 0.55f, 0.45f),
    /**
     * Gesture navigation (a thin bar at the bottom, the back gesture's zones along both sides) instead of the
     * 3-button bar (bottom in portrait, right in landscape).
     */
    val gestureNavigation: Boolean = false
) {
    lateinit var bitmap: Bitmap
        private set
    lateinit var glRect: Rect
        private set
    lateinit var hintRect: Rect
        private set
    lateinit var toolbarRect: Rect
        private set
    lateinit var activity: MainActivity
        private set

    /** Status bar height and navigation bar size in pixels at the device's density. */
    var statusBar = 0
        private set
    var navigationBar = 0
        private set

    /** The 3-button bar sits at the right in landscape; the gesture bar is always at the bottom. */
    val navigationRight: Boolean get() = landscape && !gestureNavigation

    /** With gesture navigation: the back gesture's zone along each side, pixels (0 with 3 buttons). */
    var backZone = 0
        private set

    /** The state the GL view shows, for the engine's frame: mode, scene states, Pyramid time. */
    var snapshot: ua.lab4.gles.engine.scene.LabSnapshot? = null
        private set

    /** What the engine was told the UI covers (right, bottom), pixels. */
    var covered = ua.lab4.gles.engine.camera.CoveredEdges.NONE
        private set

    /** The probed pixel in the GL view (x, y), or null. */
    var probePixel: Pair<Int, Int>? = null
        private set

    fun draw(onActivity: (MainActivity) -> Unit = {}): PhoneScreen {
        val controller = Robolectric.buildActivity(MainActivity::class.java).setup()
        activity = controller.get()
        val bars = SystemBars(activity.resources.displayMetrics.density, landscape, gestureNavigation)
        statusBar = bars.statusBar
        navigationBar = bars.navigationBar
        backZone = bars.backZone
        ModeUi.of(mode).let { shadowOf(activity).clickMenuItem(it.menuId) }
        onActivity(activity)
        val decor = activity.window.decorView
        decor.dispatchApplyWindowInsets(bars.insets())
        val gl = activity.glView!!
        gl.alpha = 0f
        decor.background = null
        activity.screen.root.setBackgroundColor(Color.TRANSPARENT)
        decor.requestLayout()
        shadowOf(android.os.Looper.getMainLooper()).idle()
        if (workbench) {
            openWorkbench(gl)
            decor.requestLayout()
            shadowOf(android.os.Looper.getMainLooper()).idle()
            // The hint grew with the probe's numbers: the GL thread gets the new cover, the reading is taken again.
            publishProbe(gl)
            decor.requestLayout()
            shadowOf(android.os.Looper.getMainLooper()).idle()
        }
        val lab = gl.engine.lab
        gl.onGlThread {
            lab.resize(gl.width, gl.height)
            lab.update(PYRAMID_TIME)
        }
        covered = gl.onGlThread { lab.covered }
        snapshot = gl.onGlThread { lab.snapshot() }
        glRect = boundsOf(gl)
        hintRect = boundsOf(activity.stageLayout!!.hintBox)
        toolbarRect = boundsOf(activity.screen.toolbar)
        bitmap = Bitmap.createBitmap(decor.width, decor.height, Bitmap.Config.ARGB_8888)
        val canvas = Canvas(bitmap)
        decor.draw(canvas)
        bars.paint(canvas, decor.width, decor.height)
        return this
    }

    /**
     * Opens the panel, switches the probe on (through the menu, as a user would) and probes [probeWorld] where it
     * shows at [PYRAMID_TIME]; then does what GlesRenderer does after a frame: hands the probe's numbers to the hint.
     */
    private fun openWorkbench(gl: LabSurfaceView) {
        activity.togglePanel()
        shadowOf(activity).clickMenuItem(ua.lab4.gles.R.id.probe)
        shadowOf(android.os.Looper.getMainLooper()).idle()
        val lab = gl.engine.lab
        val pixel = gl.onGlThread {
            lab.resize(gl.width, gl.height)
            lab.update(PYRAMID_TIME)
            val xy = FloatArray(2)
            ua.lab4.gles.engine.input.ScreenRay().project(
                lab.viewProjection,
                org.joml.Vector3f(probeWorld),
                lab.width,
                lab.height,
                xy
            )
            check(lab.probeAt(xy[0], xy[1])) { "nothing to probe at ${xy.toList()}" }
            xy[0].toInt() to xy[1].toInt()
        }
        probePixel = pixel
        publishProbe(gl)
    }

    private fun publishProbe(gl: LabSurfaceView) {
        val lab = gl.engine.lab
        val terms = ua.lab4.gles.engine.lighting.ProbeReading()
        val shown = gl.onGlThread {
            lab.update(PYRAMID_TIME)
            lab.scene.probe.read(lab.scene, terms)
        }
        activity.glView!!.probeReadout.publish(shown, terms)
        // The readout lets the hint read at most 10 times a second: let that much time pass.
        shadowOf(android.os.Looper.getMainLooper()).idleFor(java.time.Duration.ofMillis(READOUT_WAIT_MS))
    }

    /** Writes `<stem>.ui.png` (the UI with a see-through GL rectangle) and `<stem>.json` into [dir]. */
    fun save(dir: File, stem: String, language: String) {
        dir.mkdirs()
        File(dir, "$stem.ui.png").outputStream().use { bitmap.compress(Bitmap.CompressFormat.PNG, 100, it) }
        File(dir, "$stem.json").writeText(record(language).json())
    }

    /** What this screen shows, in the phone screens' one JSON shape (the engine's [ScreenRecord]). */
    fun record(language: String): ScreenRecord {
        val density = activity.resources.displayMetrics.density
        return ScreenRecord(
            mode = mode,
            landscape = landscape,
            language = language,
            deviceWidth = bitmap.width,
            deviceHeight = bitmap.height,
            density = density,
            statusBarInset = statusBar,
            navigationBarInset = navigationBar,
            navigationRight = navigationRight,
            systemBars = SystemBars(density, landscape, gestureNavigation).description,
            glRect = box(glRect),
            hintRect = box(hintRect),
            toolbarRect = box(toolbarRect),
            lightPointPixels = LightPoint.pixels(density),
            covered = covered,
            workbench = workbench,
            probePixel = probePixel,
            time = PYRAMID_TIME,
            snapshot = snapshot!!
        )
    }

    companion object {
        /** The standard phone the screens are drawn for, portrait, in dp (a Pixel-sized 411 × 914). */
        const val PHONE_WIDTH_DP = 411
        const val PHONE_HEIGHT_DP = 914

        /** The Pyramid is shown at this time (seconds), as in docs/shots. */
        const val PYRAMID_TIME = 0.2
        const val READOUT_WAIT_MS = 150L

        fun box(r: Rect) = ScreenRecord.PixelBox(r.left, r.top, r.width(), r.height())

        fun boundsOf(view: View): Rect {
            val xy = IntArray(2).also { view.getLocationInWindow(it) }
            return Rect(xy[0], xy[1], xy[0] + view.width, xy[1] + view.height)
        }
    }
}
