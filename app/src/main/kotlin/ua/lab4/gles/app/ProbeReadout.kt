package ua.lab4.gles.app

import ua.lab4.gles.engine.lighting.PhongTerms

/**
 * Hands the vector probe's numbers from the GL thread to the UI thread without allocating per frame: the GL thread
 * [publish]es after each frame into one shared [PhongTerms] (under a lock) and asks for [onChanged] only when no
 * earlier request is still waiting, so a 60 fps Pyramid posts at most once per UI turn and the UI always reads the
 * newest numbers ([read]). [onChanged] is called on the GL thread; it should post to the UI thread.
 */
class ProbeReadout(private val onChanged: () -> Unit) {
    private val lock = Any()
    private val shared = PhongTerms()
    private var shown = false
    private var pending = false

    /** GL thread: the frame just drawn showed the probe ([shown]) with [terms]; notifies when that differs. */
    fun publish(shown: Boolean, terms: PhongTerms) {
        val notify = synchronized(lock) {
            val changed = shown != this.shown || (shown && !sameNumbers(terms))
            if (changed) {
                this.shown = shown
                if (shown) shared.set(terms)
            }
            val ask = changed && !pending
            if (ask) pending = true
            ask
        }
        if (notify) onChanged()
    }

    /** UI thread: copies the newest numbers into [into]; returns whether a probe is shown. */
    fun read(into: PhongTerms): Boolean = synchronized(lock) {
        pending = false
        if (shown) into.set(shared)
        shown
    }

    private fun sameNumbers(t: PhongTerms) =
        t.color == shared.color && t.point == shared.point && t.toLight == shared.toLight && t.toEye == shared.toEye
}
