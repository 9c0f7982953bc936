package ua.lab4.gles.app

import android.graphics.Color
import org.joml.Vector3f
import org.junit.Assert.assertEquals
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.GraphicsMode
import ua.lab4.gles.app.screens.PhoneScreen
import ua.lab4.gles.engine.input.EdgeStrip
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * Layout checks on the phone screens as the framework draws them (PhoneScreen: Robolectric's native graphics, the
 * system bars' insets dispatched). At 411×914 dp in Ukrainian at font scale 1.3, portrait and landscape: the hint's
 * text is not clipped and not under the navigation bar; the toolbar ends where the scene begins; nothing the app
 * draws covers the light point's pixel. Over the matrix (360×640, 411×914, 600×960 dp; font 1.0, 1.3, 2.0; en and
 * uk; gesture and 3-button navigation): the hint covers at most a third of the scene, the height control stays on
 * screen and out of the back zone, the open panel keeps its minimum with 40 % of the scene and the light visible.
 */
@RunWith(RobolectricTestRunner::class)
@GraphicsMode(GraphicsMode.Mode.NATIVE)
class ScreenLayoutTest {
    /**
     * The engine as [s] shows it: framed at the GL view's size and covered edges, in its mode, at the Pyramid's time.
     */
    private fun labOf(s: PhoneScreen) = LightingLab().apply {
        resize(s.glRect.width(), s.glRect.height())
        cover(s.covered.right, s.covered.bottom)
        restore(s.snapshot!!.copy(mode = s.mode))
        update(PhoneScreen.PYRAMID_TIME)
    }

    /** The screen pixel of [world], a point of [lab] (the engine as [s] shows it, [labOf]). */
    private fun pixelOf(s: PhoneScreen, lab: LightingLab, world: Vector3f): Pair<Int, Int> {
        val p = FloatArray(2)
        assertTrue(ScreenRay().project(lab.viewProjection, world, lab.width, lab.height, p))
        return Pair(s.glRect.left + p[0].toInt(), s.glRect.top + p[1].toInt())
    }

    /** The screen pixel of [s]'s light point. */
    private fun lightPixel(s: PhoneScreen): Pair<Int, Int> = labOf(s).let { pixelOf(s, it, Vector3f(it.scene.light)) }

    private fun each(check: (PhoneScreen) -> Unit) {
        for (landscape in listOf(false, true)) {
            val size = if (landscape) "w914dp-h411dp-land" else "w411dp-h914dp-port"
            RuntimeEnvironment.setQualifiers("uk-$size-xxhdpi")
            RuntimeEnvironment.setFontScale(1.3f)
            for (mode in Mode.entries) check(PhoneScreen(mode, landscape).draw())
        }
    }

    @Test
    fun `the hint's text fits, above the navigation bar`() = each { s ->
        val hint = s.activity.screen.hint
        val layout = hint.layout
        val name = "${s.mode} ${if (s.landscape) "landscape" else "portrait"}"
        assertTrue("$name: hint laid out", layout != null && layout.lineCount >= 2)
        val textBottom = hint.paddingTop + layout.getLineBottom(layout.lineCount - 1)
        assertTrue("$name: last line at $textBottom clipped by ${hint.height}", textBottom <= hint.height)
        val screenBottom = s.bitmap.height - if (s.landscape) 0 else s.navigationBar
        assertTrue("$name: hint ${s.hintRect} under the navigation bar", s.hintRect.bottom <= screenBottom)
        if (s.landscape) {
            assertTrue("$name: hint under the side bar", s.hintRect.right <= s.bitmap.width - s.navigationBar)
        }
        assertTrue(
            "$name: the hint (${s.hintRect.height()} px, ${layout.lineCount} lines) leaves most of the scene visible",
            s.hintRect.height() < s.glRect.height() * 0.4
        )
        // In the render, the hint's row just above its bottom edge is the hint's translucent dark, not a bar.
        val px = s.bitmap.getPixel(s.hintRect.centerX(), s.hintRect.bottom - 2)
        assertEquals("$name: the hint's own background at its bottom", 0x99, Color.alpha(px))
    }

    @Test
    fun `the toolbar ends where the scene begins, and its title fits`() = each { s ->
        val name = "${s.mode} ${if (s.landscape) "landscape" else "portrait"}"
        assertEquals("$name: GL view starts at the toolbar's bottom", s.toolbarRect.bottom, s.glRect.top)
        assertTrue("$name: toolbar below... the status bar", s.activity.screen.toolbar.paddingTop >= s.statusBar)
        // The render is see-through just below the toolbar (the scene shows there), opaque just above its bottom.
        val x = s.glRect.centerX() / 2
        assertEquals("$name: scene visible under the toolbar", 0, Color.alpha(s.bitmap.getPixel(x, s.glRect.top + 2)))
        assertEquals("$name: toolbar opaque", 255, Color.alpha(s.bitmap.getPixel(x, s.toolbarRect.bottom - 2)))
    }

    @Test
    fun `nothing covers the light point's pixel`() = each { s ->
        if (s.mode == Mode.NINE_CUBES) return@each // its light is the camera: not drawn
        val (x, y) = lightPixel(s)
        val name = "${s.mode} ${if (s.landscape) "landscape" else "portrait"} light at ($x, $y)"
        assertTrue("$name: inside the GL view", s.glRect.contains(x, y))
        val (w, h) = s.glRect.width() to s.glRect.height()
        assertTrue("$name: not under the edge strip", x - s.glRect.left < w - EdgeStrip.width(w, h))
        assertTrue("$name: not under the hint", y < s.hintRect.top)
        assertEquals("$name: the UI is see-through there", 0, Color.alpha(s.bitmap.getPixel(x, y)))
    }

    @Test
    fun `the open workbench leaves the light, the probed point and most of the scene visible`() {
        for (landscape in listOf(false, true)) {
            val size = if (landscape) "w914dp-h411dp-land" else "w411dp-h914dp-port"
            RuntimeEnvironment.setQualifiers("uk-$size-xxhdpi")
            RuntimeEnvironment.setFontScale(1.3f)
            val s = PhoneScreen(Mode.PYRAMID, landscape, workbench = true).draw()
            val name = "workbench ${if (landscape) "landscape" else "portrait"}"
            val panel = s.activity.workbench!!.panel
            val panelRect = PhoneScreen.boundsOf(panel)
            val screenBottom = s.bitmap.height - if (landscape) 0 else s.navigationBar
            val screenRight = s.bitmap.width - if (landscape) s.navigationBar else 0
            assertTrue("$name: panel $panelRect above the navigation bar", panelRect.bottom <= screenBottom)
            assertTrue("$name: panel $panelRect left of the side bar", panelRect.right <= screenRight)
            val stripLeft = s.glRect.right - EdgeStrip.width(s.glRect.width(), s.glRect.height())
            assertTrue("$name: the edge strip stays free", !landscape || panelRect.right <= stripLeft + 1)
            // Of the GL view beside the edge strip, the panel and the hint leave at least 45 % to the scene.
            val strip = EdgeStrip.width(s.glRect.width(), s.glRect.height())
            val share = (s.glRect.width() - s.covered.right) / (s.glRect.width() - strip) *
                (s.glRect.height() - s.covered.bottom) / s.glRect.height()
            assertTrue(
                "$name: ${"%.2f".format(share)} of the scene visible (GL ${s.glRect}, covered ${s.covered}, " +
                    "hint ${s.hintRect.height()} px, panel ${panelRect.height()} px)",
                share >= 0.45f
            )
            val lab = labOf(s)
            for ((what, world) in listOf(
                "light" to Vector3f(lab.scene.light),
                "probe" to Vector3f(lab.scene.probe.worldPoint(lab.scene))
            )) {
                val (x, y) = pixelOf(s, lab, world)
                assertTrue("$name: $what at ($x, $y) inside the GL view", s.glRect.contains(x, y))
                assertEquals(
                    "$name: the UI is see-through at the $what ($x, $y)",
                    0,
                    Color.alpha(s.bitmap.getPixel(x, y))
                )
            }
            val hint = s.activity.screen.hint.text.toString()
            assertTrue("$name: the probe's numbers in the hint: $hint", hint.contains("Зонд: θ"))
            val layout = s.activity.screen.hint.layout
            val textBottom = s.activity.screen.hint.paddingTop + layout.getLineBottom(layout.lineCount - 1)
            assertTrue("$name: the hint's text is not clipped", textBottom <= s.activity.screen.hint.height)
        }
    }

    /** One phone of the matrix: portrait size in dp, font scale, language, navigation. */
    private data class Phone(val w: Int, val h: Int, val font: Float, val language: String, val gestures: Boolean)

    /**
     * The matrix: 360×640, 411×914 and a 600×960 tablet at font scale 1.0, 1.3 and 2.0 in Ukrainian (the longer
     * language) with gesture navigation; and the hardest phone (360×640, font 2.0) in English and with 3 buttons.
     */
    private val matrix = buildList {
        for ((w, h) in listOf(360 to 640, 411 to 914, 600 to 960)) {
            for (font in listOf(1f, 1.3f, 2f)) add(Phone(w, h, font, "uk", gestures = true))
        }
        add(Phone(360, 640, 2f, "en", gestures = true))
        add(Phone(360, 640, 2f, "uk", gestures = false))
        add(Phone(360, 640, 2f, "en", gestures = false))
    }

    private fun onEveryPhone(check: (Phone, Boolean) -> Unit) {
        for (phone in matrix) {
            for (landscape in listOf(false, true)) {
                val size = if (landscape) "w${phone.h}dp-h${phone.w}dp-land" else "w${phone.w}dp-h${phone.h}dp-port"
                RuntimeEnvironment.setQualifiers("${phone.language}-$size-xxhdpi")
                RuntimeEnvironment.setFontScale(phone.font)
                check(phone, landscape)
            }
        }
    }

    @Test
    fun `over the matrix the hint covers at most a third, the height control and the light stay free`() =
        onEveryPhone { phone, landscape ->
            val s = PhoneScreen(Mode.DIFFUSE, landscape, gestureNavigation = phone.gestures).draw()
            val name = "$phone ${if (landscape) "landscape" else "portrait"}"
            assertTrue(
                "$name: hint ${s.hintRect} over a third of ${s.glRect}",
                s.hintRect.height() <= s.glRect.height() / 3 + 1
            )
            val screen = android.graphics.Rect(
                0,
                0,
                s.bitmap.width,
                s.bitmap.height - if (s.navigationRight) 0 else s.navigationBar
            )
            if (s.navigationRight) screen.right -= s.navigationBar
            assertTrue("$name: hint ${s.hintRect} on screen $screen", screen.contains(s.hintRect))
            val control = PhoneScreen.boundsOf(s.activity.stageLayout!!.heightControl)
            assertTrue("$name: height control $control on screen", screen.contains(control))
            assertTrue(
                "$name: height control $control out of the back zone",
                control.right <= s.bitmap.width - s.backZone
            )
            assertTrue(
                "$name: height control $control is 48 dp",
                control.height() >= 48 * s.activity.resources.displayMetrics.density
            )
            assertTrue(
                "$name: the hint does not cover the control",
                !android.graphics.Rect.intersects(control, s.hintRect)
            )
            val (x, y) = lightPixel(s)
            assertTrue("$name: light at ($x, $y) free of the hint ${s.hintRect}", !s.hintRect.contains(x, y))
            assertTrue("$name: light at ($x, $y) free of the control $control", !control.contains(x, y))
            assertEquals("$name: the UI is see-through at the light", 0, Color.alpha(s.bitmap.getPixel(x, y)))
        }

    @Test
    fun `over the matrix the open panel keeps its minimum on screen and 40 percent of the scene stays visible`() =
        onEveryPhone { phone, landscape ->
            val s = PhoneScreen(Mode.PYRAMID, landscape, workbench = true, gestureNavigation = phone.gestures).draw()
            val name = "$phone ${if (landscape) "landscape" else "portrait"} workbench"
            val density = s.activity.resources.displayMetrics.density
            val panel = PhoneScreen.boundsOf(s.activity.workbench!!.panel)
            val screen = android.graphics.Rect(
                0,
                0,
                s.bitmap.width,
                s.bitmap.height - if (s.navigationRight) 0 else s.navigationBar
            )
            if (s.navigationRight) screen.right -= s.navigationBar
            assertTrue("$name: panel $panel on screen $screen", screen.contains(panel))
            val usable = if (landscape) panel.width() else panel.height()
            val stage = if (landscape) s.glRect.width() else s.glRect.height()
            assertTrue("$name: panel $usable px", usable >= minOf(160 * density, 0.35f * stage) - 1)
            val control = PhoneScreen.boundsOf(s.activity.stageLayout!!.heightControl)
            assertTrue(
                "$name: the panel leaves the height control free",
                !android.graphics.Rect.intersects(control, panel)
            )
            val controlFoot = s.glRect.right - control.left
            val share = (s.glRect.width() - s.covered.right) / (s.glRect.width() - controlFoot) *
                (s.glRect.height() - s.covered.bottom) / s.glRect.height()
            assertTrue("$name: ${"%.2f".format(share)} of the scene visible", share >= 0.4f)
            val (x, y) = lightPixel(s)
            assertEquals("$name: the light at ($x, $y) is not covered", 0, Color.alpha(s.bitmap.getPixel(x, y)))
        }
}
