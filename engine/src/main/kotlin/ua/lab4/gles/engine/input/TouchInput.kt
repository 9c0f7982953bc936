package ua.lab4.gles.engine.input

/**
 * One touch sample as the scenes and their controllers ([LightDragController], [FlightController]) get it: the
 * centroid ([x], [y], pixels, origin top-left) of the [pointerCount] pointers down after the event (0 = all up or
 * cancelled), whether it [adjusts] (height or pitch, [GestureRouter]) rather than drags, and the view's size.
 * Mutable and reused by LightingLab: no allocation per touch.
 */
internal class TouchInput {
    var x: Float = 0f
    var y: Float = 0f
    var pointerCount: Int = 0
    var adjusts: Boolean = false
    var width: Int = 1
    var height: Int = 1

    /** Sets every field at once; returns this. */
    @Suppress("LongParameterList")
    fun set(x: Float, y: Float, pointerCount: Int, adjusts: Boolean, width: Int, height: Int): TouchInput {
        this.x = x
        this.y = y
        this.pointerCount = pointerCount
        this.adjusts = adjusts
        this.width = width
        this.height = height
        return this
    }
}
