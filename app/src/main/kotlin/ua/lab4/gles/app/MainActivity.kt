package ua.lab4.gles.app

import android.app.Activity
import android.app.ActivityManager
import android.content.pm.ApplicationInfo
import android.os.Bundle
import android.util.TypedValue
import android.view.Gravity
import android.view.Menu
import android.view.MenuItem
import android.widget.FrameLayout
import android.widget.TextView
import ua.lab4.gles.R
import ua.lab4.gles.engine.gl.CheckedGl
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.scene.AnimationClock
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * Lab4_GLES: a menu of four lighting modes over a GL view, with a hint overlay. No GL code here: the view and the
 * engine do the drawing; this class forwards lifecycle, menu and saved state. UI thread only.
 */
class MainActivity : Activity() {
    /** Animation time for the Pyramid; runs only while the activity is resumed. */
    val clock = AnimationClock()

    /** The GL view, or null on a device without OpenGL ES 3. */
    var glView: LabSurfaceView? = null
        private set

    /** The text over the GL view: the mode's formula and gestures, or an error. */
    lateinit var overlay: TextView
        private set

    /** The options menu once created, so the checked item can follow the mode. */
    private var modeMenu: Menu? = null

    /** Why nothing can be drawn (shaders or a GL error), or null; while set it stays on screen in every mode. */
    private var failure: String? = null

    /** The mode shown (the UI thread's copy; the engine's is on the GL thread). */
    var mode: Mode = Mode.DIFFUSE
        private set

    override fun onCreate(savedInstanceState: Bundle?) {
        super.onCreate(savedInstanceState)
        val root = FrameLayout(this)
        overlay = createOverlay()
        if (!supportsGles3()) {
            overlay.setText(R.string.no_gles3)
            overlay.gravity = Gravity.CENTER
            root.addView(overlay, FrameLayout.LayoutParams(MATCH, MATCH))
            setContentView(root)
            return
        }
        val lab = restoreLab(savedInstanceState)
        mode = lab.mode
        val view = setupSurfaceView(lab)
        root.addView(view, FrameLayout.LayoutParams(MATCH, MATCH))
        root.addView(overlay, FrameLayout.LayoutParams(MATCH, WRAP, Gravity.BOTTOM))
        setContentView(root)
        showMode(mode)
    }

    private fun supportsGles3(): Boolean {
        val manager = getSystemService(ACTIVITY_SERVICE) as ActivityManager?
        return (manager?.deviceConfigurationInfo?.reqGlEsVersion ?: 0) >= GLES3_VERSION
    }

    private fun restoreLab(savedInstanceState: Bundle?): LightingLab {
        val lab = LightingLab()
        LabStateBundle.read(savedInstanceState)?.let { (snapshot, seconds) ->
            lab.restore(snapshot)
            clock.restore(seconds)
        }
        return lab
    }

    private fun setupSurfaceView(lab: LightingLab): LabSurfaceView {
        val debuggable = applicationInfo.flags and ApplicationInfo.FLAG_DEBUGGABLE != 0
        val gl = if (debuggable) CheckedGl(AndroidGl()) else AndroidGl()
        val view = LabSurfaceView(this, LightingRenderer(gl, lab), clock) { message ->
            runOnUiThread {
                failure = message
                showHint()
            }
        }
        glView = view
        return view
    }

    private fun createOverlay() = TextView(this).apply {
        setTextSize(TypedValue.COMPLEX_UNIT_SP, HINT_TEXT_SP)
        setTextColor(HINT_TEXT_COLOR)
        setBackgroundColor(HINT_BACKGROUND)
        val pad = (HINT_PADDING_DP * resources.displayMetrics.density).toInt()
        setPadding(pad, pad, pad, pad)
    }

    private fun showMode(newMode: Mode) {
        mode = newMode
        val ui = ModeUi.of(newMode)
        title = getString(ui.title)
        showHint()
        glView?.showMode(newMode)
        modeMenu?.let(::checkCurrentMode)
    }

    /** The overlay: the mode's name, formula and gestures, or why nothing can be drawn. */
    private fun showHint() {
        val ui = ModeUi.of(mode)
        overlay.text =
            failure?.let { getString(R.string.render_failed, it) } ?: "${getString(ui.title)}\n${getString(ui.hint)}"
    }

    /** Checks the current mode's item; the menu's single-choice group unchecks the others. */
    private fun checkCurrentMode(menu: Menu) {
        menu.findItem(ModeUi.of(mode).menuId)?.isChecked = true
    }

    override fun onResume() {
        super.onResume()
        clock.resume()
        glView?.onResume()
    }

    override fun onPause() {
        glView?.onPause()
        clock.pause()
        super.onPause()
    }

    override fun onCreateOptionsMenu(menu: Menu): Boolean {
        if (glView == null) return false
        menuInflater.inflate(R.menu.modes, menu)
        modeMenu = menu
        checkCurrentMode(menu)
        return super.onCreateOptionsMenu(menu)
    }

    override fun onOptionsItemSelected(item: MenuItem): Boolean {
        val ui = ModeUi.ofMenuId(item.itemId) ?: return super.onOptionsItemSelected(item)
        showMode(ui.mode)
        return true
    }

    override fun onSaveInstanceState(outState: Bundle) {
        super.onSaveInstanceState(outState)
        glView?.let { LabStateBundle.write(outState, it.latestSnapshot, clock.elapsedSeconds()) }
    }

    private companion object {
        const val GLES3_VERSION = 0x30000
        const val MATCH = FrameLayout.LayoutParams.MATCH_PARENT
        const val WRAP = FrameLayout.LayoutParams.WRAP_CONTENT
        const val HINT_TEXT_SP = 14f
        const val HINT_PADDING_DP = 12f
        const val HINT_TEXT_COLOR = 0xFFEEEEEE.toInt()
        const val HINT_BACKGROUND = 0x99000000.toInt()
    }
}
