package ua.lab4.gles.app.screen

import android.annotation.TargetApi
import android.app.Activity
import android.os.Build
import android.window.OnBackInvokedCallback
import android.window.OnBackInvokedDispatcher

/**
 * Android 13+: while the workbench panel is open ([follow] true), Back closes it ([close]) instead of leaving the
 * app: an OnBackInvokedCallback registered only while it is open, so an app-level Back still leaves (and the
 * system can show its predictive animation). Make it only on 13+ (its class is new there); before 13, and on 13+
 * without predictive back, MainActivity.onBackPressed does the same. UI thread only.
 */
@TargetApi(Build.VERSION_CODES.TIRAMISU)
class PanelBackCallback(private val activity: Activity, private val close: () -> Unit) {
    private val callback = OnBackInvokedCallback { close() }
    private var registered = false

    /** Registers the callback while [open], unregisters it otherwise. */
    fun follow(open: Boolean) {
        if (open == registered) return
        val dispatcher = activity.onBackInvokedDispatcher
        if (open) {
            dispatcher.registerOnBackInvokedCallback(OnBackInvokedDispatcher.PRIORITY_DEFAULT, callback)
        } else {
            dispatcher.unregisterOnBackInvokedCallback(callback)
        }
        registered = open
    }
}
