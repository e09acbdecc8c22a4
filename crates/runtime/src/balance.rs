//! Client-side load balancing over DNS, for replicas behind a headless Kubernetes Service:
//! `dns:///HOST:PORT` resolves HOST to every address it has, balances calls across them
//! (power of two choices over the ready ones), and re-resolves periodically, so replicas
//! that scale up or down are followed. One HTTP/2 connection to a ClusterIP would instead pin
//! every call to whichever pod it reached first.
use anyhow::Context as _;
use std::collections::HashSet;
use std::net::SocketAddr;
use std::time::Duration;
use tonic::transport::Channel;
use tonic::transport::channel::Change;

/// The URL prefix that asks for DNS balancing (gRPC's own name-resolution syntax).
pub const DNS_SCHEME: &str = "dns:///";

/// How often the addresses are looked up again.
pub const RERESOLVE_EVERY: Duration = Duration::from_secs(10);

/// Whether `url` asks for DNS balancing.
pub fn is_dns_target(url: &str) -> bool {
    url.starts_with(DNS_SCHEME)
}

/// A lazily connecting channel over every address of `dns:///HOST:PORT`, plaintext (TLS with
/// `STAR_TLS_CA` set, verified against HOST); it follows the addresses every
/// [`RERESOLVE_EVERY`] until the channel is dropped. Errors for a malformed target or a host
/// that resolves to nothing.
pub async fn dns_balanced_channel(url: &str) -> anyhow::Result<Channel> {
    balanced_channel(url, RERESOLVE_EVERY, |host, port| async move {
        Ok(tokio::net::lookup_host((host.as_str(), port))
            .await?
            .collect())
    })
    .await
}

/// [`dns_balanced_channel`] with its resolver and re-resolution period given (tests).
pub async fn balanced_channel<R, F>(
    url: &str,
    every: Duration,
    resolve: R,
) -> anyhow::Result<Channel>
where
    R: Fn(String, u16) -> F + Send + 'static,
    F: std::future::Future<Output = std::io::Result<HashSet<SocketAddr>>> + Send,
{
    let target = url
        .strip_prefix(DNS_SCHEME)
        .with_context(|| format!("'{url}': a DNS target is {DNS_SCHEME}HOST:PORT"))?;
    let (host, port) = target
        .rsplit_once(':')
        .and_then(|(h, p)| Some((h.to_owned(), p.parse::<u16>().ok()?)))
        .filter(|(h, _)| !h.is_empty() && !h.contains('/'))
        .with_context(|| format!("'{url}': a DNS target is {DNS_SCHEME}HOST:PORT"))?;
    let tls = std::env::var_os(crate::CLIENT_CA_ENV).is_some();
    let first = resolve(host.clone(), port)
        .await
        .with_context(|| format!("'{url}': cannot resolve {host}"))?;
    anyhow::ensure!(!first.is_empty(), "'{url}': {host} has no address");
    let origin = format!("https://{host}:{port}");
    let endpoint = move |addr: SocketAddr| -> anyhow::Result<tonic::transport::Endpoint> {
        let scheme = if tls { "https" } else { "http" };
        let endpoint = crate::client_endpoint(&format!("{scheme}://{addr}"))?
            .connect_timeout(Duration::from_secs(5));
        if !tls {
            return Ok(endpoint);
        }
        // Certificates name the service, not each pod's address.
        Ok(endpoint.origin(origin.parse().context("bad host for TLS")?))
    };
    // Inserts for new addresses, removals for those gone.
    let diff = move |now: HashSet<SocketAddr>, known: &mut HashSet<SocketAddr>| {
        let mut changes: Vec<Change<SocketAddr, tonic::transport::Endpoint>> = known
            .difference(&now)
            .map(|gone| Change::Remove(*gone))
            .collect();
        for new in now.difference(known) {
            match endpoint(*new) {
                Ok(e) => changes.push(Change::Insert(*new, e)),
                Err(e) => tracing::warn!(addr = %new, error = %e, "cannot make an endpoint"),
            }
        }
        *known = now;
        changes
    };
    let (channel, sender) = Channel::balance_channel::<SocketAddr>(64);
    let mut known = HashSet::new();
    for change in diff(first, &mut known) {
        sender
            .send(change)
            .await
            .context("the balancer stopped before it started")?;
    }
    tokio::spawn(async move {
        loop {
            tokio::time::sleep(every).await;
            if sender.is_closed() {
                return; // every clone of the channel was dropped
            }
            match resolve(host.clone(), port).await {
                // An empty or failed lookup keeps the last addresses: a DNS hiccup must not
                // empty the balancer.
                Ok(now) if !now.is_empty() => {
                    for change in diff(now, &mut known) {
                        if sender.send(change).await.is_err() {
                            return;
                        }
                    }
                }
                Ok(_) => tracing::warn!(%host, "no address; keeping the last ones"),
                Err(e) => {
                    tracing::warn!(%host, error = %e, "lookup failed; keeping the last addresses")
                }
            }
        }
    });
    Ok(channel)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn malformed_targets_are_clear_errors() {
        for bad in [
            "dns:///",
            "dns:///host",
            "dns:///host:port",
            "dns:///:50051",
            "http://x:1",
        ] {
            let err = dns_balanced_channel(bad).await.unwrap_err().to_string();
            assert!(err.contains("HOST:PORT"), "{bad}: {err}");
        }
    }
}
