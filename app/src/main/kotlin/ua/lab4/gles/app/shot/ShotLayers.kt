package ua.lab4.gles.app.shot

import android.graphics.Bitmap
import android.graphics.Canvas
import android.os.Handler
import android.view.PixelCopy
import android.view.SurfaceView
import android.view.Window
import ua.lab4.gles.engine.scene.ScreenRecord

/**
 * The two layers of what the phone shows, read back with PixelCopy: the GL view's last frame (its SurfaceView's
 * surface, at the view's size) and the app's window (the UI, the GL view a see-through hole in it). Asked on the UI
 * thread; PixelCopy answers on [handler] (the UI thread's), and so does [copy]'s callback. Nothing is read until a
 * shot asks.
 */
class ShotLayers(private val window: Window, private val handler: Handler) {
    /** The GL view's frame and the window's UI, both in the window's pixels. */
    class Layers(val frame: Bitmap, val ui: Bitmap)

    /**
     * Copies [gl]'s frame, then the window, and calls [done] with both, or with null and the failure's one-line
     * reason (PixelCopy's result code: e.g. no frame drawn yet).
     */
    fun copy(gl: SurfaceView, glRect: ScreenRecord.PixelBox, done: (Layers?, String?) -> Unit) {
        val decor = window.decorView
        if (gl.width <= 0 || gl.height <= 0 || decor.width <= 0 || decor.height <= 0) {
            return done(null, "the screen is not laid out")
        }
        val frame = Bitmap.createBitmap(gl.width, gl.height, Bitmap.Config.ARGB_8888)
        PixelCopy.request(gl, frame, { glResult ->
            if (glResult != PixelCopy.SUCCESS) return@request done(null, reason("GL view", glResult))
            val ui = Bitmap.createBitmap(decor.width, decor.height, Bitmap.Config.ARGB_8888)
            PixelCopy.request(window, ui, { uiResult ->
                if (uiResult != PixelCopy.SUCCESS) return@request done(null, reason("window", uiResult))
                if (!ShotPicture.hasHole(ui.width, ui.height, { x, y -> ui.getPixel(x, y) }, glRect)) drawUi(ui)
                done(Layers(frame, ui), null)
            }, handler)
        }, handler)
    }

    /** The window's views drawn here, the GL view's rectangle cleared (SurfaceView's own drawing): the UI layer. */
    private fun drawUi(ui: Bitmap) {
        ui.eraseColor(0)
        window.decorView.draw(Canvas(ui))
    }

    private fun reason(what: String, result: Int): String = "PixelCopy of the $what: " + when (result) {
        PixelCopy.ERROR_SOURCE_NO_DATA -> "no frame drawn yet"
        PixelCopy.ERROR_SOURCE_INVALID -> "no surface"
        PixelCopy.ERROR_TIMEOUT -> "timed out"
        PixelCopy.ERROR_DESTINATION_INVALID -> "the picture cannot hold it"
        else -> "error $result"
    }
}
